memories:
  pool:
    type: double
    container: max
    initial: 3
codelets:
  w: {type: test.source, outputs: {out: pool}}
