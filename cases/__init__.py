"""Case files of the registry (TOML), installed as taichi_slosh.cases."""
