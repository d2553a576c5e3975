memories:
  reward: double
codelets:
  src: {type: test.source, outputs: {out: reward}}
  sink: {type: test.sink, inputs: {in: rewrd}}
