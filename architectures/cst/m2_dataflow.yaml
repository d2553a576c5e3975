# M2 (architectures/m2.yaml) with a threaded mind in dataflow order (issue 29, item 4):
# every codelet runs on its own thread in each cycle, and two codelets that share a memory
# one of them writes keep the order of the synchronous cycle (the later waits for the
# earlier). Each codelet then reads what it reads in m2.yaml's cycle, so the learner pairs
# the features, action and reward of one cycle and M2 learns; the run repeats to the bit for
# a seed. It differs from m2.yaml's bits only by the random numbers: each thread draws from
# its own stream (docs/concepts.md, "Threaded cycles"). Compare m2_threaded.yaml (free
# order: faster, not reproducible, does not learn).
extends: m2_threaded.yaml
name: M2_dataflow
description: M2 with a threaded mind in dataflow order (reproducible, learns)

run:
  cycle_order: dataflow
