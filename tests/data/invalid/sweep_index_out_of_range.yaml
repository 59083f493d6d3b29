# an index beyond the list
name: friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[9].friction": [0.3, 0.5]
