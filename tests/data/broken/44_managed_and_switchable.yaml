# expect: 4:78: contacts[1] (hand).managed: a managed contact is not switchable: impose a zero force to release it
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {name: hand, type: point, position: [0.3, 0, 1], friction: 0.5, managed: true, switchable: true}
objectives:
  - {type: force_norm}
