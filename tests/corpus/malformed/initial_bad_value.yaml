memories:
  v: {type: vector, initial: [1, two, 3]}
