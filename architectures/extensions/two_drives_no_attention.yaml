# The two-drive agent of two_drives.yaml without motivated attention: M1's station percepts
# (nearest station of any need) instead of perception.need_stations. The comparison of
# docs/extensions.md: with the same world, reward and training, this one does not learn to
# serve both needs.
extends: two_drives.yaml
name: TWO_DRIVES_NO_ATTENTION
description: two_drives.yaml with M1's station percepts (no motivated attention)

codelets:
  station_percepts:
    type: perception.stations
    group: perception
    inputs: {position: position, distances: distances}
    outputs: {percept: percept}
