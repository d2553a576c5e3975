name: orphan
extends: parents/bsae.yaml
