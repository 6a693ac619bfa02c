h = pd.read_csv(REPORT + 'line_histogram.csv')
fig, ax = plt.subplots(figsize=(8, 3.5))
ax.bar(h['bin_low'], h['core'], width=0.02, align='edge', color='#5a4030', label='cores')
ax.bar(h['bin_low'], h['fringe'], width=0.02, align='edge', bottom=h['core'], color='#bbbbbb', label='fringe')
for v in ({BRIGHTNESS_LOW}, {BRIGHTNESS_HIGH}):
    ax.axvline(v, ls='--')
ax.set_xlabel('brightness'); ax.legend()
fig.savefig(FIGURES + 'line_histogram.png', dpi=100); display(Image(FIGURES + 'line_histogram.png'))
