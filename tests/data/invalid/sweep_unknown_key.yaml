# a misspelt sweep key
name: friction
problem: ../../../problems/brick.yaml
gird:
  "contacts[*].friction": [0.3, 0.5]
