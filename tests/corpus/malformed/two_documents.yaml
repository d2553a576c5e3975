name: first
memories: {a: double}
---
name: second
