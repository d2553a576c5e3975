name: typo
memories:
  a: double
codelet:
  c: {type: test.source, outputs: {out: a}}
