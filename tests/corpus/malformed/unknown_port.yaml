memories: {a: double}
codelets:
  src:
    type: test.source
    outputs:
      outt: a
