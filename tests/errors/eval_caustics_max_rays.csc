// caustics { max_rays } must allow at least one ray.
global_settings {
  caustics { density 1000 max_rays 0 }
}
