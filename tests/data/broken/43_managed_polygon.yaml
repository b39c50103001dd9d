# expect: 3:101: contacts[0] (foot).managed: only a point-like contact (one force, no other variables) can be managed (its imposed force is one 3D force), not a polygon contact
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, managed: true}
objectives:
  - {type: force_norm}
