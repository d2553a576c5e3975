memories: {k: double}
codelets:
  src:
    type: test.source
    outputs: {out: k}
    threshold: 2
