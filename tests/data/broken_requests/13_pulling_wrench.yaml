# Not malformed but impossible: the feet would have to pull.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, -100]}
expect: 'infeasible: '
