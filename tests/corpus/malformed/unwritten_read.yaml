memories:
  a: double
  b: double
codelets:
  src: {type: test.source, outputs: {out: a}}
  sink: {type: test.sink, inputs: {in: b}}
