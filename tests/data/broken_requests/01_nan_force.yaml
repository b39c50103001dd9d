# A wrench with NaN in its force.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, .nan], moment: [0, -17.6, 0]}
expect: 'invalid_input: NaN or Inf in the wrench'
