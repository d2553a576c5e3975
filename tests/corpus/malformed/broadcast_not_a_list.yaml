memories: {a: double}
codelets:
  src: {type: test.source, outputs: {out: a}, broadcast: a}
