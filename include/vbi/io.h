/* vbi/io.h: numeric tables and time series read from text files.
 *
 * A table is CSV or whitespace separated (the first line that is not a
 * comment decides: a comma makes it CSV), with '#' comment lines and blank
 * lines anywhere, and an optional header line.  The first line is a header
 * when none of its fields is a number, a data row when all are; a line
 * that mixes both is refused (a headerless file whose first row has a bad
 * cell would otherwise lose that row).  Numbers follow the grammar of
 * vbi/common.h; surrounding spaces of a CSV cell are ignored.  A UTF-8
 * byte-order mark at the start of the file is skipped; a NUL byte, a line
 * longer than VBI_IO_LINE_MAX, a row whose field count differs from the
 * first line's, or a header naming a column twice is refused, with the
 * line.  Cells are checked only in the columns used, so a text column
 * elsewhere does no harm.
 */
#ifndef VBI_IO_H
#define VBI_IO_H

#include <stddef.h>

#include "vbi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VBI_IO_LINE_MAX ((size_t)1 << 20)  /* bytes in one line */
#define VBI_IO_CELLS_MAX ((size_t)1 << 24) /* rows x columns of one table (128 MiB of doubles) */
/* Steps of a uniform time column may differ from the mean step by this
 * fraction (room for printed rounding, not for jitter). */
#define VBI_IO_STEP_TOL 1e-3

/* Why a read failed: the line (0 when no line applies) and a sentence
 * without the file name, e.g. "column 'av': 'x1' is not a number". */
typedef struct {
  size_t line;
  char msg[256];
} vbi_io_error;

typedef struct {
  size_t ncol, nrow;
  int header;         /* 1 when the first line named the columns */
  size_t header_line; /* the header's source line (0: no header) */
  char **names;       /* ncol names (the header's, or "1", "2", ...) */
  double *data;       /* nrow x ncol, row-major; NaN where a cell is not a number */
  size_t *line;       /* nrow source line numbers */
  size_t *bad_line;   /* per column: the first line with a cell that is not a number (0: none) */
  char **bad_text;    /* per column: that cell */
  size_t *word_line;  /* per column: the first line with a cell neither a number nor empty (0: none) */
  char **word_text;   /* per column: that cell */
} vbi_table;

/* Reads a file (path) or a buffer (text, len bytes).  VBI_EIO when the
 * file cannot be opened or read (msg: the system's reason), VBI_EFORMAT
 * for malformed text, VBI_ENOMEM (also past VBI_IO_CELLS_MAX).  On failure
 * *t is empty.  err may be NULL. */
int vbi_io_table_read(const char *path, vbi_table *t, vbi_io_error *err);
int vbi_io_table_parse(const char *text, size_t len, vbi_table *t, vbi_io_error *err);
void vbi_io_table_free(vbi_table *t);

/* The column named sel, or number sel (1-based) when no column has that
 * name, with every cell a number: VBI_ENOTFOUND, or VBI_EFORMAT naming
 * the first bad cell's line. */
int vbi_io_table_column(const vbi_table *t, const char *sel, size_t *col, vbi_io_error *err);
/* The same for a column of optional values: every cell a number or empty
 * (an empty CSV cell reads NaN in data); VBI_EFORMAT names the first cell
 * that is neither. */
int vbi_io_table_column_optional(const vbi_table *t, const char *sel, size_t *col, vbi_io_error *err);

/* The columns a file of names[0..nn-1] may have, the first nreq of them
 * required: a header, each column named once, none unknown.  col[i] gets
 * the table column of names[i] (t->ncol when an optional one is absent).
 * VBI_EFORMAT with the header's line ("unknown column 'speed' (the
 * columns are ...)", "no column 'x_m' (required: ...)", "the first line
 * must name the columns (...)"). */
int vbi_io_table_columns(const vbi_table *t, const char *const *names, size_t nn, size_t nreq, size_t *col,
                         vbi_io_error *err);

/* A time series: a time column and a value column of a table. */
typedef struct {
  size_t n;
  double *t, *x;   /* n samples */
  size_t *line;    /* their source lines */
  char column[64]; /* the value column's name */
} vbi_io_series;

/* Reads columns tcol and col of a file: at least min_samples rows,
 * strictly increasing time, and when uniform is nonzero steps within
 * VBI_IO_STEP_TOL of the mean step (VBI_EFORMAT with the line). */
int vbi_io_series_read(const char *path, const char *tcol, const char *col, size_t min_samples, int uniform,
                       vbi_io_series *s, vbi_io_error *err);
void vbi_io_series_free(vbi_io_series *s);
/* 1 when every step of s is within VBI_IO_STEP_TOL of the mean step,
 * which *dt receives (s->n >= 2). */
int vbi_io_series_uniform(const vbi_io_series *s, double *dt);

#ifdef __cplusplus
}
#endif
#endif
