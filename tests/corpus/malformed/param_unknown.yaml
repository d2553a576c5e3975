memories: {k: double, x: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    params:
      alpa: 0.1
    inputs: {a: k, b: k}
    outputs: {sum: x}
