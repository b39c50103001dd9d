# expect: test:6:42: objectives[0].contacts: contact 'hand' is a point contact; cop_margin needs a polygon contact (forces at its vertices)
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: cop_margin, r1: 30, contacts: [foot, hand]}
