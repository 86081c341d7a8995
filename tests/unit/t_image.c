/*
 * t_image: the film writers and readers.  Round trips must land within the
 * quantisation step of each format (derived below, never taken from the
 * code), the sRGB law must hold at its published points, the files must
 * carry what the formats promise (checked from the raw bytes, without the
 * libraries), and a failed write must leave an old file byte-identical with
 * no temporary beside it.
 */
#include "cscene.h"

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "image/film.h"

//////////////////////////// Helpers ////////////////////////////

/* Each test gets a fresh directory, removed with everything in it. */
struct fixture {
	char dir[64];
	char path[128];
};

static int make_dir(void **state)
{
	struct fixture *fx = cs_calloc(1, sizeof *fx);
	const char *tmp = getenv("TMPDIR");
	snprintf(fx->dir, sizeof fx->dir, "%s/t_image.XXXXXX",
		 tmp && *tmp && strlen(tmp) < 40 ? tmp : "/tmp");
	if (!mkdtemp(fx->dir))
		return -1;
	*state = fx;
	return 0;
}

static int remove_dir(void **state)
{
	struct fixture *fx = *state;
	chmod(fx->dir, 0700);
	DIR *d = opendir(fx->dir);
	for (struct dirent *e; d && (e = readdir(d));) {
		char p[400];
		snprintf(p, sizeof p, "%s/%s", fx->dir, e->d_name);
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			unlink(p);
	}
	if (d)
		closedir(d);
	rmdir(fx->dir);
	cs_free(fx);
	return 0;
}

static const char *in_dir(struct fixture *fx, const char *name)
{
	snprintf(fx->path, sizeof fx->path, "%s/%s", fx->dir, name);
	return fx->path;
}

static int count_entries(const char *dir)
{
	int n = 0;
	DIR *d = opendir(dir);
	assert_non_null(d);
	for (struct dirent *e; (e = readdir(d));)
		n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
	closedir(d);
	return n;
}

/* splitmix64: reproducible values in [0, 1), good from any seed. */
static double uniform(uint64_t *s)
{
	uint64_t z = (*s += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	z ^= z >> 31;
	return (double)(z >> 11) / 9007199254740992.0;
}

static void fill_uniform(struct film *f, double lo, double hi, uint64_t seed)
{
	for (size_t i = 0; i < (size_t)f->width * f->height * 4; i++)
		f->rgba[i] = (float)(lo + (hi - lo) * uniform(&seed));
}

static char *slurp(const char *path, size_t *len)
{
	FILE *fp = fopen(path, "rb");
	assert_non_null(fp);
	fseek(fp, 0, SEEK_END);
	*len = (size_t)ftell(fp);
	rewind(fp);
	char *buf = cs_malloc(*len + 1);
	assert_int_equal(fread(buf, 1, *len, fp), *len);
	buf[*len] = '\0';
	fclose(fp);
	return buf;
}

static void spit(const char *path, const char *text)
{
	FILE *fp = fopen(path, "wb");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

static bool contains(const char *buf, size_t len, const void *needle, size_t n)
{
	for (size_t i = 0; i + n <= len; i++)
		if (memcmp(buf + i, needle, n) == 0)
			return true;
	return false;
}

/* Diagnostics go to a memory buffer while a test looks at them. */
static char *diag_buf;
static size_t diag_len;
static FILE *diag_capture(void)
{
	FILE *f = open_memstream(&diag_buf, &diag_len);
	assert_non_null(f);
	diag_set_stream(f);
	return f;
}

static void diag_release(FILE *f)
{
	diag_set_stream(NULL);
	fclose(f);
	free(diag_buf);	/* open_memstream's buffer comes from malloc */
	diag_buf = NULL;
}

/* The nearest half-precision value (11 significant bits, normal range),
 * computed without any half type: the step is 2^(e-10) for |x| in
 * [2^e, 2^(e+1)). */
static double nearest_half(double x)
{
	if (x == 0)
		return 0;
	double step = ldexp(1.0, ilogb(x) - 10);
	return nearbyint(x / step) * step;
}

//////////////////////////// sRGB law ////////////////////////////

static void t_srgb_known_points(void **state)
{
	(void)state;
	assert_true(image_srgb_encode(0.0) == 0.0);
	assert_true(fabs(image_srgb_encode(1.0) - 1.0) < 1e-12);
	/* 12.92 * 0.0031308 = 0.040449936, and the power branch agrees. */
	assert_true(fabs(image_srgb_encode(0.0031308) - 0.040449936) < 1e-9);
	assert_true(fabs(1.055 * pow(0.0031308, 1 / 2.4) - 0.055 -
			 0.040449936) < 1e-7);
	assert_true(fabs(image_srgb_encode(0.5) - 0.735357) < 1e-6);
	assert_true(fabs(image_srgb_decode(0.735357) - 0.5) < 1e-6);
	assert_true(fabs(image_srgb_decode(0.5) - 0.214041) < 1e-6);
	assert_true(fabs(image_srgb_decode(0.04045) - 0.04045 / 12.92) < 1e-12);
}

static void t_srgb_inverse_and_monotone(void **state)
{
	(void)state;
	double prev = -1;
	for (int i = 0; i <= 10000; i++) {
		double x = i / 10000.0;
		double e = image_srgb_encode(x);
		assert_true(e > prev);
		assert_true(fabs(image_srgb_decode(e) - x) < 1e-12);
		prev = e;
	}
}

//////////////////////////// PNG ////////////////////////////

/* Written values differ from the film by at most half a code step, in the
 * encoded domain for colour and directly for alpha (which PNG keeps
 * linear).  Float storage of the film adds far less than 1e-7. */
static void check_png_round_trip(struct fixture *fx, int bits)
{
	struct film f, g;
	assert_true(film_init(&f, 61, 23));
	fill_uniform(&f, 0, 1, 7 + (uint64_t)bits);
	struct image_write_options o = { bits, true, IMG_REC2020 };
	const char *path = in_dir(fx, "rt.png");
	assert_true(image_write(&f, path, &o));
	assert_true(image_read(path, &g));
	assert_int_equal(g.width, f.width);
	assert_int_equal(g.height, f.height);
	double tol = 0.5 / (bits == 16 ? 65535.0 : 255.0) + 1e-7;
	double worst = 0;
	for (size_t i = 0; i < (size_t)f.width * f.height * 4; i++) {
		double a = f.rgba[i], b = g.rgba[i];
		if (i % 4 != 3) {
			a = image_srgb_encode(a);
			b = image_srgb_encode(b);
		}
		worst = fmax(worst, fabs(a - b));
	}
	assert_true(worst <= tol);
	film_fini(&f);
	film_fini(&g);
}

static void t_png8_round_trip(void **state)
{
	check_png_round_trip(*state, 8);
}

static void t_png16_round_trip(void **state)
{
	check_png_round_trip(*state, 16);
}

/* IHDR holds bit depth at byte 24 and colour type (6 = RGBA) at 25. */
static void check_png_header(struct fixture *fx, int bits)
{
	struct film f;
	assert_true(film_init(&f, 3, 2));
	struct image_write_options o = { bits, true, IMG_REC2020 };
	const char *path = in_dir(fx, "h.png");
	assert_true(image_write(&f, path, &o));
	size_t len;
	char *buf = slurp(path, &len);
	assert_true(len > 33);
	assert_memory_equal(buf, "\x89PNG\r\n\x1a\n", 8);
	assert_memory_equal(buf + 12, "IHDR", 4);
	assert_int_equal((unsigned char)buf[24], bits);
	assert_int_equal((unsigned char)buf[25], 6);
	/* the colour space: sRGB, perceptual intent, and for readers that
	 * know no sRGB chunk its gAMA (1/2.2) and cHRM (BT.709, D65) as
	 * PNG 1.2 (section 11.3.3.5) says an sRGB file carries them */
	assert_true(contains(buf, len, "sRGB\0", 5));
	assert_true(contains(buf, len, "gAMA\0\0\xb1\x8f", 8));
	static const unsigned char chrm[] = { 'c', 'H', 'R', 'M',
		0, 0, 0x7a, 0x26, 0, 0, 0x80, 0x84,	/* white 31270 32900 */
		0, 0, 0xfa, 0, 0, 0, 0x80, 0xe8,	/* red 64000 33000 */
		0, 0, 0x75, 0x30, 0, 0, 0xea, 0x60,	/* green 30000 60000 */
		0, 0, 0x3a, 0x98, 0, 0, 0x17, 0x70 };	/* blue 15000 6000 */
	assert_true(contains(buf, len, (const char *)chrm, sizeof chrm));
	cs_free(buf);
	film_fini(&f);
}

static void t_png_header(void **state)
{
	check_png_header(*state, 8);
	check_png_header(*state, 16);
}

static void t_png_clamps(void **state)
{
	struct film f, g;
	assert_true(film_init(&f, 4, 1));
	const float in[4] = { -0.5f, 2.0f, NAN, INFINITY };
	const float want[4] = { 0, 1, 0, 1 };
	for (int x = 0; x < 4; x++)
		for (int c = 0; c < 4; c++)
			film_pixel(&f, x, 0)[c] = in[x];
	const char *path = in_dir(*state, "clamp.png");
	assert_true(image_write(&f, path, NULL));
	assert_true(image_read(path, &g));
	for (int x = 0; x < 4; x++)
		for (int c = 0; c < 4; c++)
			assert_true(film_pixel(&g, x, 0)[c] == want[x]);
	film_fini(&f);
	film_fini(&g);
}

//////////////////////////// EXR ////////////////////////////

/* Values of both signs from 1e-3 to 3e4, zero, and exact halves. */
static void fill_wide(struct film *f)
{
	uint64_t s = 99;
	for (size_t i = 0; i < (size_t)f->width * f->height * 4; i++) {
		double v = exp(log(1e-3) + (log(3e4) - log(1e-3)) * uniform(&s));
		f->rgba[i] = (float)(uniform(&s) < 0.5 ? -v : v);
	}
	f->rgba[0] = 0;
	f->rgba[1] = 1;
	f->rgba[2] = 1.0f / 3;
	f->rgba[3] = 1024.5f;
}

static void t_exr_half_round_trip(void **state)
{
	struct film f, g;
	assert_true(film_init(&f, 45, 37));	/* not a multiple of 16 rows */
	fill_wide(&f);
	struct image_write_options o = { 8, true, IMG_REC709 };
	const char *path = in_dir(*state, "half.exr");
	assert_true(image_write(&f, path, &o));
	assert_true(image_read(path, &g));
	assert_int_equal(g.width, 45);
	assert_int_equal(g.height, 37);
	for (size_t i = 0; i < (size_t)f.width * f.height * 4; i++) {
		double x = f.rgba[i], y = g.rgba[i];
		assert_true(fabs(y - x) <= ldexp(fabs(x), -11));
		assert_true(y == nearest_half(x));
	}
	assert_true(g.rgba[2] != 1.0f / 3);	/* stored as half, not float */
	film_fini(&f);
	film_fini(&g);
}

static void t_exr_float_round_trip(void **state)
{
	struct film f, g;
	assert_true(film_init(&f, 33, 19));
	fill_wide(&f);
	f.rgba[4] = 1e30f;
	f.rgba[5] = -1e-30f;
	f.rgba[6] = INFINITY;
	f.rgba[7] = 0.1f;
	struct image_write_options o = { 8, false, IMG_REC709 };
	const char *path = in_dir(*state, "float.exr");
	assert_true(image_write(&f, path, &o));
	assert_true(image_read(path, &g));
	assert_int_equal(g.width, 33);
	assert_int_equal(g.height, 19);
	/* an infinity is written as the largest float (issue 18) */
	assert_true(g.rgba[6] == FLT_MAX);
	f.rgba[6] = FLT_MAX;
	assert_memory_equal(f.rgba, g.rgba,
			    sizeof(float) * 4 * (size_t)f.width * f.height);
	film_fini(&f);
	film_fini(&g);
}

/* The header is plain bytes: "compression" holds 3 for ZIP, and the
 * "channels" list has A B G R, each name followed by its int32 type. */
static void check_exr_header(struct fixture *fx, bool half)
{
	struct film f;
	assert_true(film_init(&f, 2, 2));
	struct image_write_options o = { 8, half, IMG_REC2020 };
	const char *path = in_dir(fx, "h.exr");
	assert_true(image_write(&f, path, &o));
	size_t len;
	char *buf = slurp(path, &len);
	assert_memory_equal(buf, "\x76\x2f\x31\x01", 4);
	assert_true(contains(buf, len, "compression\0compression\0\1\0\0\0\3",
			     29));
	char type = half ? 1 : 2;
	for (const char *c = "ABGR"; *c; c++) {
		char entry[6] = { *c, 0, type, 0, 0, 0 };
		assert_true(contains(buf, len, entry, sizeof entry));
	}
	cs_free(buf);
	film_fini(&f);
}

/* The default primaries are BT.2020: a colour outside sRGB (a green like
 * a 530 nm line's, R and B negative) comes back as it went, and the file
 * declares its primaries and D65 white in the chromaticities attribute
 * (type chromaticities, 32 bytes: eight floats).  That the pixels are
 * BT.2020 in the file, tests/cli/exr_colour.sh reads with ImageMagick. */
static void t_exr_rec2020(void **state)
{
	struct film f, g;
	assert_true(film_init(&f, 2, 1));
	float line[4] = { -0.3f, 1.2f, -0.1f, 1 }, red[4] = { 1, 0, 0, 1 };
	memcpy(film_pixel(&f, 0, 0), line, sizeof line);
	memcpy(film_pixel(&f, 1, 0), red, sizeof red);
	struct image_write_options o = { 8, false, IMG_REC2020 };
	const char *path = in_dir(*state, "wide.exr");
	assert_true(image_write(&f, path, &o));
	assert_true(image_read(path, &g));
	for (int k = 0; k < 4; k++) {
		assert_true(fabs(film_pixel(&g, 0, 0)[k] - line[k]) < 1e-6);
		assert_true(fabs(film_pixel(&g, 1, 0)[k] - red[k]) < 1e-6);
	}
	size_t len;
	char *buf = slurp(path, &len);
	const char attr[] = "chromaticities\0chromaticities\0\x20\0\0\0";
	assert_true(contains(buf, len, attr, sizeof attr - 1));
	float want[8] = { 0.708f, 0.292f, 0.170f, 0.797f, 0.131f, 0.046f,
			  0.3127f, 0.3290f };
	assert_true(contains(buf, len, (const char *)want, sizeof want));
	cs_free(buf);
	film_fini(&f);
	film_fini(&g);
}

static void t_exr_header(void **state)
{
	check_exr_header(*state, true);
	check_exr_header(*state, false);
}

//////////////////////////// Atomic writes ////////////////////////////

static void t_missing_directory(void **state)
{
	struct fixture *fx = *state;
	struct film f;
	assert_true(film_init(&f, 2, 2));
	const char *path = in_dir(fx, "no/such/dir/out.png");
	FILE *d = diag_capture();
	assert_false(image_write(&f, path, NULL));
	fflush(d);
	char want[200];
	snprintf(want, sizeof want, "cscene: error: cannot write '%s': ", path);
	assert_non_null(diag_buf);
	assert_memory_equal(diag_buf, want, strlen(want));
	diag_release(d);
	assert_int_equal(count_entries(fx->dir), 0);
	film_fini(&f);
}

/* Tries both formats over an existing file; the exit status says how many
 * writes wrongly succeeded. */
static int try_writes(const char *png, const char *exr)
{
	struct film f;
	film_init(&f, 64, 64);
	fill_uniform(&f, 0, 1, 5);
	diag_set_stream(fopen("/dev/null", "w"));
	return image_write(&f, png, NULL) + image_write(&f, exr, NULL);
}

/* Root ignores directory permissions, so the writes run in a child that
 * has given them up. */
static void t_read_only_directory(void **state)
{
	struct fixture *fx = *state;
	char png[128], exr[128];
	snprintf(png, sizeof png, "%s/old.png", fx->dir);
	snprintf(exr, sizeof exr, "%s/old.exr", fx->dir);
	spit(png, "an old png\n");
	spit(exr, "an old exr\n");
	assert_int_equal(chmod(fx->dir, 0555), 0);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))
			_exit(99);
		_exit(try_writes(png, exr));
	}
	int status;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status));
	assert_int_equal(WEXITSTATUS(status), 0);
	size_t len;
	char *old = slurp(png, &len);
	assert_string_equal(old, "an old png\n");
	cs_free(old);
	old = slurp(exr, &len);
	assert_string_equal(old, "an old exr\n");
	cs_free(old);
	assert_int_equal(count_entries(fx->dir), 2);
}

/* A file size limit makes write() fail part way through the image, after
 * the temporary exists: the path of a disk that fills up. */
static void t_failure_mid_write(void **state)
{
	struct fixture *fx = *state;
	char png[128], exr[128];
	snprintf(png, sizeof png, "%s/old.png", fx->dir);
	snprintf(exr, sizeof exr, "%s/old.exr", fx->dir);
	spit(png, "an old png\n");
	spit(exr, "an old exr\n");
	struct rlimit saved, small;
	assert_int_equal(getrlimit(RLIMIT_FSIZE, &saved), 0);
	small = saved;
	small.rlim_cur = 4096;	/* 64x64 noise needs far more */
	void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
	FILE *d = diag_capture();
	struct film f;
	film_init(&f, 64, 64);
	fill_uniform(&f, 0, 1, 5);
	bool png_ok = image_write(&f, png, NULL);
	bool exr_ok = image_write(&f, exr, NULL);
	setrlimit(RLIMIT_FSIZE, &saved);
	signal(SIGXFSZ, old_handler);
	fflush(d);
	assert_false(png_ok);
	assert_false(exr_ok);
	assert_non_null(strstr(diag_buf, "cannot write"));
	diag_release(d);
	size_t len;
	char *old = slurp(png, &len);
	assert_string_equal(old, "an old png\n");
	cs_free(old);
	old = slurp(exr, &len);
	assert_string_equal(old, "an old exr\n");
	cs_free(old);
	assert_int_equal(count_entries(fx->dir), 2);
	film_fini(&f);
}

static void t_replaces_existing_file(void **state)
{
	struct fixture *fx = *state;
	const char *path = in_dir(fx, "new.exr");
	spit(path, "an old exr\n");
	struct film f, g;
	film_init(&f, 5, 5);
	fill_uniform(&f, 0.5, 1, 3);
	mode_t mask = umask(022);
	bool ok = image_write(&f, path, NULL);
	umask(mask);
	assert_true(ok);
	struct stat st;
	assert_int_equal(stat(path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0644);	/* not mkstemp's 0600 */
	assert_true(image_read(path, &g));
	/* the default: half floats in BT.2020, back to sRGB within a few
	 * half steps */
	assert_true(fabs(g.rgba[0] - f.rgba[0]) <= ldexp(fabs(f.rgba[0]), -9));
	assert_int_equal(count_entries(fx->dir), 1);
	film_fini(&f);
	film_fini(&g);
}

//////////////////////////// Names and sizes ////////////////////////////

static void t_format_from_name(void **state)
{
	(void)state;
	assert_int_equal(image_format_from_name("a.png"), IMG_PNG);
	assert_int_equal(image_format_from_name("dir/A.PNG"), IMG_PNG);
	assert_int_equal(image_format_from_name("x.y.Exr"), IMG_EXR);
	assert_int_equal(image_format_from_name("out.png.tmp"), IMG_UNKNOWN);
	assert_int_equal(image_format_from_name("dir.png/out"), IMG_UNKNOWN);
	assert_int_equal(image_format_from_name(".png"), IMG_UNKNOWN);
	assert_int_equal(image_format_from_name("png"), IMG_UNKNOWN);
}

static void t_unknown_extension(void **state)
{
	struct fixture *fx = *state;
	struct film f;
	film_init(&f, 2, 2);
	FILE *d = diag_capture();
	assert_false(image_write(&f, in_dir(fx, "out.tiff"), NULL));
	fflush(d);
	assert_non_null(strstr(diag_buf, "'.tiff'"));
	assert_non_null(strstr(diag_buf, ".png"));
	assert_non_null(strstr(diag_buf, ".exr"));
	assert_false(image_write(&f, in_dir(fx, "out"), NULL));
	diag_release(d);
	assert_int_equal(count_entries(fx->dir), 0);
	film_fini(&f);
}

static void t_film_sizes(void **state)
{
	(void)state;
	struct film f;
	assert_false(film_init(&f, 0, 5));
	assert_false(film_init(&f, 5, -1));
	assert_false(film_init(&f, FILM_MAX_SIDE + 1, 1));
	assert_false(film_init(&f, FILM_MAX_SIDE, FILM_MAX_SIDE));
	assert_true(film_init(&f, 3, 2));
	for (int i = 0; i < 3 * 2 * 4; i++)
		assert_true(f.rgba[i] == 0);
	assert_true(film_pixel(&f, 2, 1) == f.rgba + 20);
	film_fini(&f);
	assert_null(f.rgba);
}

static void t_read_errors(void **state)
{
	struct fixture *fx = *state;
	struct film g;
	const char *path = in_dir(fx, "not.png");
	spit(path, "this is not a png file\n");
	FILE *d = diag_capture();
	assert_false(image_read(path, &g));
	path = in_dir(fx, "not.exr");
	spit(path, "this is not an exr file\n");
	assert_false(image_read(path, &g));
	assert_false(image_read(in_dir(fx, "missing.exr"), &g));
	fflush(d);
	assert_non_null(strstr(diag_buf, "cannot read"));
	assert_non_null(strstr(diag_buf, "not.png"));
	assert_non_null(strstr(diag_buf, "not.exr"));
	assert_non_null(strstr(diag_buf, "missing.exr"));
	diag_release(d);
}

#define T(name) cmocka_unit_test_setup_teardown(name, make_dir, remove_dir)

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_srgb_known_points),
		cmocka_unit_test(t_srgb_inverse_and_monotone),
		T(t_png8_round_trip),
		T(t_png16_round_trip),
		T(t_png_header),
		T(t_png_clamps),
		T(t_exr_half_round_trip),
		T(t_exr_float_round_trip),
		T(t_exr_header),
		T(t_exr_rec2020),
		T(t_missing_directory),
		T(t_read_only_directory),
		T(t_failure_mid_write),
		T(t_replaces_existing_file),
		cmocka_unit_test(t_format_from_name),
		T(t_unknown_extension),
		cmocka_unit_test(t_film_sizes),
		T(t_read_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
