# a value that makes a variant invalid
name: friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[*].friction": [0.3, -0.5]
