# A wrench with an infinite moment.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], moment: [.inf, 0, 0]}
expect: 'invalid_input: NaN or Inf in the wrench'
