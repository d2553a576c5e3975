memories: {a: double, b: double}
codelets:
  src: {type: test.source, outputs: {out: a}}
  src: {type: test.source, outputs: {out: b}}
