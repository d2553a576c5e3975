memories:
  a: {type: double, initial: 1}
codelets:
  sink:
    type: test.sink
    inptus: {in: a}
