name: alias
description: &loop [*loop]
