memories: {k: double}
codelets:
  src:
    type: test.source
    outputs: {out: k}
    enabled: sometimes
