memories: {k: double, x: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    params:
      count: 3
      alpha: 1.5
    inputs: {a: k, b: k}
    outputs: {sum: x}
