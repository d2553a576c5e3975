memories: {a: double}
codelets:
  src: test.source
