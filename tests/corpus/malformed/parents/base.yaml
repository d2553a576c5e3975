# A good parent for the corpus files that extend one.
memories:
  k: double
  x: double
codelets:
  source: {type: test.source, outputs: {out: k}}
  adder: {type: test.add, inputs: {a: k, b: k}, outputs: {sum: x}}
