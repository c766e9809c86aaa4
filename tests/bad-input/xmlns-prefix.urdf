<robot xmlns:xmlns="t"/>
