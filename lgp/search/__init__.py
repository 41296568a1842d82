"""The LGP tree search over skeletons (Toussaint & Lopes 2017, multi-bound): symbolic nodes
expanded best-first, geometric bounds evaluated lazily and cached, infeasible prefixes pruned."""
