/* log_bin.c: imfb and layout-described logs for imufreq_log_read() (see log_bin.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "imufreq/imfb.h"
#include "decompress.h"
#include "imufreq/layout.h"
#include "log_bin.h"
#include "readall.h"

int log_bin_read(int fd, const char *name, const unsigned char *head, size_t head_len,
                 const char *layout, int force_imfb, struct imufreq_series **out,
                 int *handled, struct imufreq_error *err)
{
	*out = NULL;
	*handled = 1;
	if (layout) {
		struct imufreq_layout *l = NULL;
		int rc = imufreq_layout_load(layout, &l, err);
		if (rc)
			return rc;
		char *buf;
		size_t len;
		rc = imufreq_read_all_fd(fd, name, head, head_len, IMUFREQ_LAYOUT_DATA_MAX, &buf, &len,
		                         err);
		if (!rc) /* a compressed binary log (decompress.h) */
			rc = log_decompress_buffer(&buf, &len, name, IMUFREQ_LAYOUT_DATA_MAX, err);
		if (!rc) {
			rc = imufreq_layout_decode(l, buf, len, name, out, err);
			free(buf);
		}
		imufreq_layout_free(l);
		return rc;
	}
	/* A file cut inside the magic is still an imfb file (the reader says it is cut). */
	int partial = head_len > 0 && head_len < IMUFREQ_IMFB_MAGIC_LEN &&
	              memcmp(head, IMUFREQ_IMFB_MAGIC, head_len) == 0;
	if (!force_imfb && !partial && !imufreq_imfb_probe(head, head_len)) {
		*handled = 0;
		return IMUFREQ_OK;
	}
	/* The imfb reader streams: give it a FILE on its own descriptor. */
	int fd2 = dup(fd);
	FILE *fp = fd2 >= 0 ? fdopen(fd2, "rb") : NULL;
	if (!fp) {
		int e = errno;
		if (fd2 >= 0)
			close(fd2);
		return imufreq_error_set(err, e == ENOMEM ? IMUFREQ_ENOMEM : IMUFREQ_EIO,
		                         "%s: cannot read: %s", name, strerror(e));
	}
	int rc = imufreq_imfb_read_stream(fp, name, head, head_len, out, err);
	fclose(fp);
	return rc;
}
