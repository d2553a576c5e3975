memories: {a: double}
codelets:
  src:
    outputs: {out: a}
