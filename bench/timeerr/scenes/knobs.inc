// knobs.inc: the settings bench/run sweeps, each set with -D NAME=VALUE
// (the defaults below when not):
//   Density_Scale  multiplies the scene's light-pass density (1)
//   Spectral       spectral_samples, wavelengths per dispersive split (6)
//   Kernel         0: adaptive splats; R > 0: caustics { fixed_kernel R }
//   Caustics       1: light pass on; 0: off (the caustic mask's render)
//   Deposit        1: as usual; 0: the light pass deposits nothing and the
//                  casters shadow by the eye pass's shadow rays (the base
//                  the light tracer's caustics are added to)
//   Max_Rays       the light pass's ray budget, caustics { max_rays } (the
//                  scene's or cscene's default when not set)
//   View_Density   caustics { view_density }: 0 (the bench's default)
//                  shoots the density uniformly, so that a sweep's points
//                  and references differ in density alone; 1 lets the view
//                  drop and thin the rays (issue 22)
// A scene includes this file, then calls Bench_Settings(its own density).
#ifndef (Density_Scale) #declare Density_Scale = 1; #end
#ifndef (Spectral) #declare Spectral = 6; #end
#ifndef (Kernel) #declare Kernel = 0; #end
#ifndef (Caustics) #declare Caustics = 1; #end
#ifndef (Deposit) #declare Deposit = 1; #end
#ifndef (View_Density) #declare View_Density = 0; #end

#macro Bench_Settings(Density)
  global_settings {
    assumed_gamma 1
    spectral_samples Spectral
    caustics {
      Caustics
      density Density * Density_Scale
      #if (Kernel > 0) fixed_kernel Kernel #end
      #if (Deposit = 0) min_power 2 negative_shadows off #end
      #ifdef (Max_Rays) max_rays Max_Rays #end
      view_density View_Density
    }
  }
#end
