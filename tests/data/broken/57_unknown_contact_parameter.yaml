# expect: 3:92: contacts[0] (foot).stiffness: unknown key; expected one of: active, effort_point, friction, friction_model, link, managed, max_normal_force, min_normal_force, name, position, ramp_time, rectangle, rectangle_center, rpy, switchable, type, vertices
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, stiffness: 1e5}
objectives:
  - {type: force_norm}
