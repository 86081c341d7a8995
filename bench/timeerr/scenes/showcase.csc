// showcase.csc: a stdlib showcase scene under bench/run's knobs.  Scene
// names it (-D Scene=prism.csc); quality.inc's high preset sets depths and
// powers, and Density_Scale replaces its caustic scale (1 is the scene's
// medium density), Spectral its spectral samples.  quality.inc is read once,
// so the scene's own #include of it keeps these values.  View_Density as in
// knobs.inc's Bench_Settings (0: uniform shooting, so that the sweep's
// points and the references differ in density alone; it was left out here,
// so the showcase scenes were view-fitted).
#version 3.7;
#include "knobs.inc"
#declare quality = "high";
#include "quality.inc"
#declare Quality_Caustic_Scale = Density_Scale;
#declare Quality_Spectral_Samples = Spectral;
#include Scene
global_settings {
  spectral_samples Spectral
  caustics {
    Caustics
    #if (Kernel > 0) fixed_kernel Kernel #end
    #if (Deposit = 0) min_power 2 negative_shadows off #end
    #ifdef (Max_Rays) max_rays Max_Rays #end
    view_density View_Density
  }
}
