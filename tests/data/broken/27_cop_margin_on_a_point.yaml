# expect: test:6:42: objectives[0].contacts: contact 'hand' is a point contact; cop_margin needs a polygon contact (forces at its vertices) or a surface contact (a CoP variable)
contacts:
  - {name: hand, type: point, position: [0.3, 0, 0.9], friction: 0.5}
  - {name: other, type: polygon, position: [0, 0.2, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: cop_margin, r1: 30, contacts: [hand, other]}
