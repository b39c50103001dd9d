# expect: 6:36: objectives[0].contacts: contact 'hand' is a point contact; cop_tracking needs a polygon contact (forces at its vertices)
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {name: hand, type: point, position: [0.3, 0, 1], friction: 0.5}
objectives:
  - {type: cop_tracking, contacts: [hand]}
