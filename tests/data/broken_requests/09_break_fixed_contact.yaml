# Breaking a contact the stack did not make switchable.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_foot, active: false}]}
expect: "invalid_input: contact 'left_foot': active = false needs a switchable contact"
