# cmake -DSOURCE_DIR=... -DOUT_DIR=... -P make_corpus.cmake: the fuzzers' seed corpora.
# Files are flattened to "<dir>_<name>" so that experiments/exp01.yaml and
# published/exp01.yaml stay two seeds.
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR}/architecture ${OUT_DIR}/weights ${OUT_DIR}/multi_agent
     ${OUT_DIR}/live_request)
file(GLOB_RECURSE arch_files ${SOURCE_DIR}/architectures/*.yaml
     ${SOURCE_DIR}/tests/corpus/malformed/*.yaml ${SOURCE_DIR}/tests/corpus/malformed/*/*.yaml)
foreach(f ${arch_files})
  file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
  string(REPLACE "/" "_" flat ${rel})
  configure_file(${f} ${OUT_DIR}/architecture/${flat} COPYONLY)
endforeach()
file(GLOB weight_files ${SOURCE_DIR}/tests/fuzz/seeds/weights/*)
foreach(f ${weight_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${OUT_DIR}/weights/${name} COPYONLY)
endforeach()
# The multi-agent experiments (and their agent files), as the multi-agent target's seeds.
file(GLOB multi_files ${SOURCE_DIR}/architectures/multi_agent/*.yaml)
foreach(f ${multi_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${OUT_DIR}/multi_agent/${name} COPYONLY)
endforeach()
file(GLOB request_files ${SOURCE_DIR}/tests/fuzz/seeds/live_request/*)
foreach(f ${request_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${OUT_DIR}/live_request/${name} COPYONLY)
endforeach()
