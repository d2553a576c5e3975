extends: [recursive_alias_parent.yaml, recursive_alias_parent.yaml]
