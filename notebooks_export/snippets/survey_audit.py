report = json.load(open(REPORT + 'report.json'))
print(json.dumps(report.get('audit', {}), indent=1)[:3000])
