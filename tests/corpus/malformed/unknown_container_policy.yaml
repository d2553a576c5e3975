memories:
  pool: {type: double, container: random_flt}
codelets:
  w: {type: test.source, outputs: {out: pool}}
