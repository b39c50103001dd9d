# Both feet moved 3 m ahead (valid entries), then a contact the stack does not
# have: nothing of the request is applied, so the next standing request still
# finds the feet under the robot (were they moved, its ZMP would be 3 m behind them).
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_foot, active: true, position: [3, 0.1, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]}, {name: right_foot, active: true, position: [3, -0.1, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]}, {name: nose, active: true}]}
expect: "invalid_input: unknown contact 'nose'"
