# Loads balancelab's exports in R as docs/data.md shows: both CSV layouts (merge() of the
# narrow samples with trials.csv on trial_id must give back the wide table), and the HDF5
# file with hdf5r, whose sample columns are dumped as raw float64 for dump_check.py.
#   Rscript r_load.R WIDE_DIR NARROW_DIR FILE.h5 OUT_DIR
args <- commandArgs(trailingOnly = TRUE)
wide <- read.csv(file.path(args[1], "samples.csv"))
narrow <- read.csv(file.path(args[2], "samples.csv"))
trials <- read.csv(file.path(args[2], "trials.csv"))
stopifnot(ncol(narrow) < ncol(wide), nrow(narrow) == nrow(wide))
merged <- merge(narrow, trials, by = "trial_id")
merged <- merged[order(merged$trial_id, merged$step), ]
wide <- wide[order(wide$trial_id, wide$step), ]
for (col in names(wide)) {
  if (!identical(wide[[col]], merged[[col]])) stop(paste("merge() differs in column", col))
}
cat(sprintf("R csv: %d rows, %d columns equal after merge()\n", nrow(wide), ncol(wide)))

library(hdf5r)
f <- H5File$new(args[3], mode = "r")
tt <- f[["trials"]]$read()
stopifnot(is.data.frame(tt), identical(as.numeric(tt$trial_id), as.numeric(trials$trial_id)))
for (id in tt$trial_id) {
  g <- f[[sprintf("trial_%d", id)]]
  for (col in names(g)) {
    v <- as.numeric(g[[col]]$read())
    writeBin(v, file.path(args[4], sprintf("trial_%d_%s.bin", id, col)), endian = "little")
  }
  stopifnot(h5attr(g[["x"]], "unit") == "m", startsWith(h5attr(g, "config_json"), "{"))
}
f$close_all()
cat(sprintf("R hdf5r: %d trials\n", nrow(tt)))
