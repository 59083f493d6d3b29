# a name that cannot name a file
name: ../friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[*].friction": [0.3, 0.5]
