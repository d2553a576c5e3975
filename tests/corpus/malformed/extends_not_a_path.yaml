extends: {file: parents/base.yaml}
