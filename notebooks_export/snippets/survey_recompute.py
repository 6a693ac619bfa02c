# The report recomputed from its own votes with campelo's Python module, where it is importable
# (build/python, or an installed prefix's dist-packages), and checked against this folder's table.
import os
try:
    import campelo
except ImportError:
    campelo = None
    print("campelo's Python module is not importable here; the tables above are the report's own.")
if campelo is not None:
    # Each input by its path from the report folder where recorded, else as the command gave it.
    inputs = [os.path.join(REPORT, i['from_report']) if 'from_report' in i else i['path']
              for i in json.load(open(REPORT + 'provenance.json'))['inputs']]
    if not inputs or not all(os.path.exists(p) for p in inputs[:2]):
        print('the report\'s inputs are not found from here:', inputs[:2])
    else:
        try:
            report = json.load(open(REPORT + 'report.json'))
            again = campelo.survey.report(inputs[0], inputs[1] if len(inputs) > 1 else '', bootstrap=200,
                                          scale=report.get('scale'), control=None,
                                          thresholds=(report['thresholds']['low'], report['thresholds']['high']))
        except campelo.InputError as e:  # a layout or columns given on the command line
            print('not recomputed:', e)
        else:
            ours = campelo.survey.questions_frame(again)['mean']
            theirs = pd.read_csv(REPORT + 'questions.csv').set_index('question')['mean']
            gap = (ours - theirs).abs().max()
            verdict = 'all agree with' if gap < 1e-3 else 'DIFFER from'  # the CSV keeps 4 decimals
            print(f'recomputed with campelo {campelo.__version__}: {len(ours)} question means '
                  f'{verdict} questions.csv (largest difference {gap:.1g})')
