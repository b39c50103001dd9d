# expect: 3:8: robot:
# expect: URDF file not found
robot: {urdf: no_such_robot.urdf}
contacts:
  - {name: foot, type: polygon, link: left_foot, rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
