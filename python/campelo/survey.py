"""The questionnaire analysis of the paper's §4 (Tables 4–6), as `campelo survey`."""
from ._campelo import survey_report


def report(votes, questions="", bootstrap=10000, seed=2011):
    """The report of a votes file (wide, long or form-export CSV) and an optional questions
    file, as the dict `campelo survey --json` writes: questions, subjects, reliability, …"""
    return survey_report(str(votes), str(questions), bootstrap, seed)


def questions_frame(result):
    """The per-question table of a report() as a pandas DataFrame, indexed by question."""
    import pandas  # optional: only this helper needs it
    return pandas.DataFrame(result["questions"]).set_index("question")


def subjects_frame(result):
    """The per-subject table of a report() as a pandas DataFrame, indexed by subject."""
    import pandas
    return pandas.DataFrame(result["subjects"]).set_index("subject")
