memories: {k: double, x: double}
codelets:
  src: {type: test.source, outputs: {out: k}}
  add:
    type: test.add
    params: {names: just_one}
    inputs: {a: k, b: k}
    outputs: {sum: x}
