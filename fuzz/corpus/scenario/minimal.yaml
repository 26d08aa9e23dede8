name: t
duration_s: 1
controllers: [pid]
