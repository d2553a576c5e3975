memories: {k: double}
codelets:
  src:
    type: test.source
    params:
      value: -.inf
    outputs: {out: k}
