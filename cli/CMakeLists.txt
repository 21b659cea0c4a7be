# cli: the sinew driver.
