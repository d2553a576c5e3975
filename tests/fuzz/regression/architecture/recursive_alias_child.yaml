extends: recursive_alias_parent.yaml
codelets: &b {x: *b}
