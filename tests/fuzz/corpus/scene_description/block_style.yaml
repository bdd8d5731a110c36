hands:
  - hand
objects:
  - name: "a b"
    size: [1, 2, 3]
