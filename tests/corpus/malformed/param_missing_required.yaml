memories: {r: double}
codelets:
  rate:
    type: test.needs_rate
    outputs: {out: r}
