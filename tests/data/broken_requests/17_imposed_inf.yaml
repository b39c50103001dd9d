# A managed hand's imposed force that is infinite.
stack: tests/data/broken_requests/managed_hand_stack.yaml
request: {force: [0, 0, 588.6], contacts: [{name: hand, active: true, position: [0.35, -0.25, 0.9], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1], imposed_force: [0, 0, .inf]}]}
expect: "invalid_input: contact 'hand': an imposed force with NaN or Inf"
