memories: {k: double, x: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    params:
      weights:
        - 1
        - two
        - 3
    inputs: {a: k, b: k}
    outputs: {sum: x}
