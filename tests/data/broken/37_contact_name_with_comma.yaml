# expect: test:4:12:
# expect: contacts[0] (left,foot).name: a contact name may not hold a comma
contacts:
  - {name: "left,foot", type: point, position: [0, 0, 1], friction: 0.5}
objectives: [{type: force_norm}]
