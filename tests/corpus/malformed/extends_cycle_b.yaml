name: b
extends:
  - extends_cycle_a.yaml
