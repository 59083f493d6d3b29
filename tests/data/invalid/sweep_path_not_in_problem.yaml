# a key path the base problem does not have
name: friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[*].frction": [0.3, 0.5]
