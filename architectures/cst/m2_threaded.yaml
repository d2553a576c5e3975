# M2 (architectures/m2.yaml) with a threaded mind (issue 29, item 4): every codelet runs on
# its own thread, all at once, in each cycle (CST's threads, paced by cycles); a run holds
# the locks of the memories the codelet uses, and the protocol reads the world between two
# cycles. Which codelet of a cycle runs first is the operating system's choice, so a reader
# may see this cycle's or the previous cycle's value: the run is not reproducible bit for
# bit (docs/concepts.md, "Threaded cycles"), unlike M2's synchronous cycle.
# The protocol is the paper's, shortened: the threads cost a wake-up and a join per cycle.
extends: ../m2.yaml
name: M2_threaded
description: M2 with a threaded mind (every codelet on its own thread each cycle)

run:
  mind: threaded
  cycle_period_ms: 0       # as fast as the threads go; > 0 paces the cycles
  episodes: 300
  max_steps: 500
  test_episodes: 8
  test_max_steps: 500
