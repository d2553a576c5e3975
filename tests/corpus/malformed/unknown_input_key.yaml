memories:
  a: {type: double, initial: 1}
codelets:
  sink:
    type: test.sink
    inputs:
      in: {memroy: a, previous: true}
