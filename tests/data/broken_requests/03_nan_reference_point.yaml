# The moment's reference point is NaN.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], moment: [0, -17.6, 0], reference_point: [0, .nan, 0]}
expect: 'invalid_input: NaN or Inf in the wrench or its reference point'
