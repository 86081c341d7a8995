/*
 * stats.c: the report of what a render did, pass by pass, in words and
 * numbers (what `cscene --stats` prints on stderr).
 */
#include "cscene.h"

#include <inttypes.h>
#include <stdio.h>

#include "cli/stats.h"
#include "render/caustics.h"
#include "render/render.h"

static double per_second(uint64_t n, double seconds)
{
	return seconds > 0 ? (double)n / seconds : 0;
}

/* The light pass's part. */
static void print_light_pass(FILE *f, const struct caustics_stats *s)
{
	if (s->skipped) {
		fprintf(f, "light pass: skipped (%zu casters, %zu lights, none "
			"seen by a light or caustics off)\n", s->ncasters,
			s->nlights);
		return;
	}
	double useful = s->rays_shot ? (double)s->rays_to_casters /
				       (double)s->rays_shot : 0;
	fprintf(f, "light pass: %zu of %zu lights, %zu casters, %d wavefront%s"
		" per light\n", s->nlights_shot, s->nlights, s->ncasters,
		s->waves, s->waves == 1 ? "" : "s");
	fprintf(f, "  rays shot %llu, reaching casters %llu (%.1f %%), "
		"sphere sampled %.3f %%%s\n", (unsigned long long)s->rays_shot,
		(unsigned long long)s->rays_to_casters, 100 * useful,
		100 * s->sphere_fraction_sampled,
		s->capped ? " (density cut to the ray budget)" : "");
	fprintf(f, "  ray traces asked %.4g, planned %.4g (max_rays), in %zu "
		"run%s holding at most %.2f MiB of splats\n", s->traces_asked,
		s->traces_planned, s->runs, s->runs == 1 ? "" : "s",
		(double)s->run_bytes / 1048576.0);
	if (s->view_pixels)
		fprintf(f, "  view: %zu of %zu item buffer pixels seen or next "
			"to seen, asking at most %.4g cells a pixel side\n",
			s->view_kept, s->view_pixels, s->view_most_cells);
	if (s->blocks_kept || s->kept_bytes)	/* an animation's */
		fprintf(f, "  blocks %zu, of them %zu splatted again from the "
			"last frame's rays (the camera moved), %.2f MiB of "
			"rays kept for the next\n", s->blocks, s->blocks_kept,
			(double)s->kept_bytes / 1048576.0);
	fprintf(f, "  splats %llu (%llu within a view texel, as %llu bins) in "
		"%zu maps, map memory %.2f MiB sparse, "
		"%.2f MiB dense (each level over its tiles' bounds)\n",
		(unsigned long long)s->splats, (unsigned long long)s->points,
		(unsigned long long)s->bins, s->nmaps,
		(double)s->map_bytes / 1048576.0,
		(double)s->dense_map_bytes / 1048576.0);
	if (s->nbeams)
		fprintf(f, "  beams %zu in media, %.2f MiB\n", s->nbeams,
			(double)s->beam_bytes / 1048576.0);
	fprintf(f, "  power sent %.6g, at receivers %.6g, in maps %.6g "
		"(energy error %.2e)\n", s->power_sent, s->power_carried,
		s->power_deposited, s->energy_error);
	if (s->power_shadow < 0)
		fprintf(f, "  of it caustics %.6g, negative shadows %.6g (the "
			"direct light over the shadows)\n",
			s->power_carried - s->power_shadow, s->power_shadow);
	fprintf(f, "  time %.3f s (trace %.3f s, splat %.3f s), cpu %.3f s "
		"(trace %.3f s, splat %.3f s)\n", s->seconds, s->trace_seconds,
		s->splat_seconds, s->trace_cpu_seconds + s->splat_cpu_seconds,
		s->trace_cpu_seconds, s->splat_cpu_seconds);
}

/* Under mpirun: how a pass's rays fell to the ranks (dynamic
 * shares, so a slower rank has fewer). */
static void print_shares(FILE *f, const char *pass, int ranks,
			 const uint64_t *rank_rays, int listed)
{
	uint64_t rays = 0;
	for (int r = 0; r < ranks && r < listed; r++)
		rays += rank_rays[r];
	fprintf(f, "ranks: %d shared the %s pass; rays by rank:", ranks, pass);
	for (int r = 0; r < ranks && r < listed; r++)
		fprintf(f, " %.1f %%", rays ? 100.0 * (double)rank_rays[r] /
					      (double)rays : 0.0);
	fprintf(f, "%s\n", ranks > listed ? " ..." : "");
}

void stats_print(FILE *f, const struct render_stats *s)
{
	uint64_t rays = s->camera_rays + s->shadow_rays + s->reflected_rays +
			s->refracted_rays + s->transmitted_rays;
	if (s->light_pass) {
		print_light_pass(f, &s->caustics);
		fprintf(f, "light pass time: %.3f s\n", s->light_seconds);
		if (s->light_reused)
			fprintf(f, "light pass: the previous frame's maps "
				"(nothing it reads changed; counts above are "
				"theirs)\n");
		if (s->caustics.ranks > 1) {
			print_shares(f, "light", s->caustics.ranks,
				     s->caustics.rank_rays, CAUSTICS_RANK_STATS);
			fprintf(f, "  %.1f MiB of splats and beams sent to "
				"other ranks, %.1f MiB of maps to every rank\n",
				(double)s->caustics.shared_bytes / (1 << 20),
				(double)s->caustics.shared_map_bytes / (1 << 20));
		}
	} else {
		fprintf(f, "light pass: off (caustics off, or no light)\n");
	}
	fprintf(f, "eye pass: %.3f s on %d thread%s, %" PRIu64 " pixels, ",
		s->eye_seconds, s->threads, s->threads == 1 ? "" : "s", s->pixels);
	if (s->adaptive_aa)
		fprintf(f, "adaptive AA (%" PRIu64 " pixels supersampled)\n",
			s->pixels_supersampled);
	else
		fprintf(f, "%d sample%s per pixel\n", s->samples,
			s->samples == 1 ? "" : "s");
	fprintf(f, "rays: %" PRIu64 " camera, %" PRIu64 " shadow, %" PRIu64
		" reflected, %" PRIu64 " refracted, %" PRIu64 " transmitted; "
		"%" PRIu64 " in all, %.2f Mrays/s\n",
		s->camera_rays, s->shadow_rays, s->reflected_rays,
		s->refracted_rays, s->transmitted_rays, rays,
		per_second(rays, s->eye_seconds) * 1e-6);
	if (s->ranks > 1)
		print_shares(f, "eye", s->ranks, s->rank_rays, RENDER_RANK_STATS);
	if (s->spectral)
		fprintf(f, "spectral: on, %d wavelengths per dispersive split, "
			"%" PRIu64 " single-wavelength rays\n",
			s->spectral_samples, s->spectral_rays);
	else
		fprintf(f, "spectral: off (no dispersive interior), RGB rays\n");
	if (s->radiosity.on)
		fprintf(f, "radiosity: %d pretrace passes, %" PRIu64 " points, "
			"%.3f s; %" PRIu64 " cached gathers; %" PRIu64
			" lookups, %" PRIu64 " gathers in all\n",
			s->radiosity.passes, s->radiosity.pretrace_points,
			s->radiosity.pretrace_seconds, s->radiosity.records,
			s->radiosity.lookups, s->radiosity.gathers);
	if (s->nonfinite_samples)
		fprintf(f, "warning: %" PRIu64 " samples were NaN or Inf (black)\n",
			s->nonfinite_samples);
}
