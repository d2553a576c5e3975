name: loop
extends: extends_self.yaml
