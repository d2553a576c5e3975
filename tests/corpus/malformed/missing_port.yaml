memories: {a: double, s: double}
codelets:
  src: {type: test.source, outputs: {out: a}}
  add:
    type: test.add
    inputs: {a: a}
    outputs: {sum: s}
