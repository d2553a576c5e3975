memories:
  - a
  - b
