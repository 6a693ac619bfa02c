lo, hi = {LOW}, {HIGH}
fig, ax = plt.subplots(figsize=(11, 4))
ax.errorbar(questions['question'], questions['mean'], yerr=[questions['mean'] - questions['ci95_low'], questions['ci95_high'] - questions['mean']], fmt='o', capsize=3)
ax.axhline(hi, ls='--', color='tab:blue'); ax.axhline(lo, ls='--', color='tab:red')
ax.set_xlabel('question'); ax.set_ylabel('mean vote'); ax.set_ylim({SCALE_LO}, {SCALE_HI})
fig.savefig(FIGURES + 'question_means.png', dpi=100); display(Image(FIGURES + 'question_means.png'))
