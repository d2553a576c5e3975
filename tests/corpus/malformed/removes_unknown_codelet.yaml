extends: parents/base.yaml
codelets:
  addr: ~
