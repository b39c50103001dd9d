# A switchable hand broken with a NaN pose: a broken contact's pose is not read.
stack: examples/stacks/hand_touch.yaml
request: {force: [0, 0, 588.6], moment: [0, -17.6, 0], contacts: [{name: right_hand, active: false, position: [.nan, 0, 0]}]}
expect: 'optimal'
