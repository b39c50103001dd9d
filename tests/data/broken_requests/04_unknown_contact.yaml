# A contact the stack does not have.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_hand, active: true}]}
expect: "invalid_input: unknown contact 'left_hand'"
