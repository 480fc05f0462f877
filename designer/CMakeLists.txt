# designer targets
