name: P
codelets: &a {x: *a}
