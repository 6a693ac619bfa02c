w = pd.read_csv(REPORT + 'line_widths.csv')
w['width_px'].describe()
