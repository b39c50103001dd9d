# The same sequence number twice: the second is refused.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], moment: [0, -17.6, 0]}
repeat_sequence: true
expect: 'invalid_input: sequence_number does not increase'
