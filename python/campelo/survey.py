"""The questionnaire analysis of the paper's §4 (Tables 4–6), as `campelo survey`."""
from ._campelo import survey_report


def report(votes, questions="", bootstrap=10000, seed=2011, scale=None, control=(5, 11),
           thresholds=None):
    """The report of a votes file (wide, long or form-export CSV) and an optional questions
    file, as the dict `campelo survey report --format json` writes: questions, subjects,
    reliability, …

    scale: (lo, hi), e.g. (1, 7); None reads the paper's 0..10 only when the votes reach 10 and
    raises InputError giving their range otherwise (as `--scale`). control: the question pair
    asked twice, or None. thresholds: (low, high) class thresholds; None: the paper's 4.5 and 6
    at the same fractions of the scale (as `--thresholds`)."""
    return survey_report(str(votes), str(questions), bootstrap, seed,
                         None if scale is None else tuple(scale),
                         None if control is None else tuple(control),
                         None if thresholds is None else tuple(thresholds))


def questions_frame(result):
    """The per-question table of a report() as a pandas DataFrame, indexed by question."""
    import pandas  # optional: only this helper needs it
    return pandas.DataFrame(result["questions"]).set_index("question")


def subjects_frame(result):
    """The per-subject table of a report() as a pandas DataFrame, indexed by subject."""
    import pandas
    return pandas.DataFrame(result["subjects"]).set_index("subject")
