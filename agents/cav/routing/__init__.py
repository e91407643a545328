"""The CAV's route service: when to ask (S_thre), fetch and check, the route it drives, timing."""
