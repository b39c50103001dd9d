# The paper's setting (§4): two 0.22 m × 0.12 m rectangular feet side by side,
# ankle 0.08 m above the sole, μ = 0.7, minimum ankle effort (eq. 17).
# Each foot frame sits on the sole, under the ankle; x forward, z up.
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
solver: {type: interior_point}
wrenches: ../motions/reaching.csv
