name: broken
memories:
  a: double
   b: double
