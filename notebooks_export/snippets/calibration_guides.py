g = pd.read_csv(REPORT + 'guides.csv')
fig, ax = plt.subplots(figsize=(5, 6))
for _, r in g.iterrows():
    c = 'magenta' if str(r['outlier']).lower() == 'true' else plt.cm.RdYlGn_r(min(abs(r['residual_deg']) / 4, 1))
    ax.annotate('', xy=(r['object_x'], r['object_y']), xytext=(r['shadow_x'], r['shadow_y']), arrowprops=dict(color=c, width=1.5, headwidth=7, headlength=7))
ax.set_xlim(g[['shadow_x', 'object_x']].values.min() - 50, g[['shadow_x', 'object_x']].values.max() + 50)
ax.set_ylim(g[['shadow_y', 'object_y']].values.max() + 50, g[['shadow_y', 'object_y']].values.min() - 50)
ax.set_aspect('equal'); fig.savefig(FIGURES + 'guides.png', dpi=100); display(Image(FIGURES + 'guides.png'))
