# expect: 3:39: contacts[0] (foot).link: a contact on a link needs `robot:` in the stack
contacts:
  - {name: foot, type: polygon, link: left_foot, rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
