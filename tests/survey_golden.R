# Golden values for the survey tests, computed with R's psych package (Debian r-cran-psych).
# Usage: Rscript tests/survey_golden.R VOTES.csv > tests/golden/survey_r.json
# The C++ test compares campelo's numbers with the committed JSON; the `survey_r_golden` ctest
# reruns this script when Rscript is installed and compares its fresh output too.
suppressPackageStartupMessages(library(psych))
args <- commandArgs(trailingOnly = TRUE)
votes <- read.csv(args[1], stringsAsFactors = FALSE)
v <- as.matrix(votes[, -1])
num <- function(x) if (is.na(x)) "null" else sprintf("%.10g", x)
q <- lapply(seq_len(ncol(v)), function(j) {
  x <- v[!is.na(v[, j]), j]
  ci <- if (length(x) >= 2 && sd(x) > 0) t.test(x)$conf.int else c(mean(x), mean(x))
  sprintf('{"question": %d, "n": %d, "mean": %s, "sd": %s, "ci95_low": %s, "ci95_high": %s}',
          j, length(x), num(mean(x)), num(sd(x)), num(ci[1]), num(ci[2]))
})
complete <- v[complete.cases(v), , drop = FALSE]
by_question <- t(complete)  # questions as targets (rows), subjects as raters (columns)
a <- suppressWarnings(psych::alpha(by_question, check.keys = FALSE, warnings = FALSE))$total$raw_alpha
icc <- psych::ICC(by_question, lmer = FALSE)$results
icc_json <- paste(sprintf('"%s": %s', c("ICC1", "ICC2", "ICC3", "ICC1k", "ICC2k", "ICC3k"), sapply(icc$ICC, num)), collapse = ", ")
fr <- friedman.test(complete)
cat(sprintf('{"questions": [%s],\n "complete_subjects": %d,\n "cronbach_alpha": %s,\n "icc": {%s},\n "friedman": {"statistic": %s, "df": %s, "p": %s}}\n',
            paste(unlist(q), collapse = ",\n  "), nrow(complete), num(a), icc_json,
            num(unname(fr$statistic)), num(unname(fr$parameter)), num(fr$p.value)))
