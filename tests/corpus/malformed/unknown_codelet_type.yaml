memories: {a: double}
codelets:
  src:
    type: test.sourse
    outputs: {out: a}
