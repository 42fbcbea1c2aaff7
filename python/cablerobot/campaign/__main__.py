"""`python -m cablerobot.campaign ...`"""

from cablerobot.campaign.cli import main

if __name__ == "__main__":
    main()
