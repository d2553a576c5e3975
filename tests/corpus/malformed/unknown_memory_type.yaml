memories:
  a: double
  b: doubel
