# ../double_support.yaml solved by the reference NLP solver: the paper's Table 1 row
# "Contact Vertices (KNITRO)", with Ipopt in KNITRO's place.
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: polygon
    position: [0.0, 0.1, 0.0]
    rpy: [0, 0, 0]
    vertices: [[0.14, 0.06], [-0.08, 0.06], [-0.08, -0.06], [0.14, -0.06]]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: polygon
    position: [0.0, -0.1, 0.0]
    rpy: [0, 0, 0]
    rectangle: [0.22, 0.12]          # same foot, written with the shorthand
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: ipopt}
wrenches: ../../motions/reaching.csv
