name: a
extends: extends_cycle_b.yaml
