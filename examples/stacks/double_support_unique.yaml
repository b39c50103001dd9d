# double_support.yaml made for a controller: one optimum that moves
# continuously with the wrench. The paper's objective leaves a line of optima
# (see the tie-break below), so two solvers, or two ticks, can return CoPs
# millimetres apart; with the tie-break the optimum is unique, and polish_all
# returns it to rounding: interior_point and ipopt agree on the CoPs to 1e-6 m
# on every row of the reaching motion (docs/config.md, "Unique answers").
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
  # The tie-break: ankle effort alone is flat along an internal lateral force
  # (+δ on one foot, −δ on the other, each CoP moved by ∓h δ / fz), so its
  # optimum is a line. A little shear penalty picks one point of it.
  - {type: force_norm, name: tie_break, weight: 1.0e-4, axis_weights: [1, 1, 0]}
solver: {type: interior_point, polish_all: true}   # the exact optimum, not one within the tolerance
wrenches: ../motions/reaching.csv
