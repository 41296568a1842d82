"""Refinement (seed §4): a skeleton becomes one trajectory program over all its keyframes
and path points; modes, collision pairs, keyframe constraints, and the IPOPT run."""
