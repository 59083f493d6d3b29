# a grid path with no value
name: friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[*].friction": []
