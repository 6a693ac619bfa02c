fig, ax = plt.subplots(figsize=(8, 3.5))
scores.set_index('name')[['lines_score', 'illumination_score', 'texture_score', 'overall_score']].plot.barh(ax=ax)
ax.set_xlim(0, 10); fig.tight_layout()
fig.savefig(FIGURES + 'scores.png', dpi=100); display(Image(FIGURES + 'scores.png'))
