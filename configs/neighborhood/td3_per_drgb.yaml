# TD3 with prioritised replay on RGB and depth (PER DRGB) in the static neighbourhood: the
# paper's best experiment. It is the paper grid's file; the paper's constants, and how four
# of them are read, are in configs/paper/common.yaml. The RGB-only variant is
#   --set env.params.depth=false
# and the ER variant is its own file, configs/paper/neighborhood/td3_er_drgb.yaml (PER's
# alpha and beta0 are not er's params).
base: ../paper/neighborhood/td3_per_drgb.yaml
run: {name: td3_per_drgb}
