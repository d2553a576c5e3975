memories: {a: double}
codelets:
  first: {type: test.source, outputs: {out: a}}
  second: {type: test.source, outputs: {out: a}}
