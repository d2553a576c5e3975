memories:
  my.memory: double
