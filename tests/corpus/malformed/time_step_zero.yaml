memories: {k: double}
codelets:
  src: {type: test.source, outputs: {out: k}, time_step_ms: 0}
