# The paper's large-scale evaluation (Section V-A, Table VI) on a generated city.
name: paper
seed: 0
network:
  net: city.net.xml
demand:
  vehicles: 300
  duration_s: 600
