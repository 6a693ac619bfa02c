result = json.load(open(REPORT + 'result.json'))
print(json.dumps({k: v for k, v in result.items() if k != 'style'}, indent=1))
