memories: {k: double, x: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    params:
      alpha: high
    inputs: {a: k, b: k}
    outputs: {sum: x}
