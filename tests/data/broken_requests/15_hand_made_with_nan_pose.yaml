# A switchable hand made with a NaN pose.
stack: examples/stacks/hand_touch.yaml
request: {force: [0, 0, 588.6], contacts: [{name: right_hand, active: true, position: [.nan, -0.25, 0.9], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]}]}
expect: "invalid_input: contact 'right_hand': a pose with NaN or Inf"
