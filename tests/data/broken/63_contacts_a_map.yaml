# expect: 2:11: contacts: expected a non-empty list of contacts
contacts: {name: foot, type: polygon}
objectives:
  - {type: force_norm}
