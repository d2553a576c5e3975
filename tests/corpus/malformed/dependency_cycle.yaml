memories: {k: double, x: double, y: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  first:
    type: test.add
    inputs: {a: y, b: k}
    outputs: {sum: x}
  second:
    type: test.add
    inputs: {a: x, b: k}
    outputs: {sum: y}
