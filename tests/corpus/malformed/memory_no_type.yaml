memories:
  a: {initial: 3}
